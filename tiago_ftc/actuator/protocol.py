"""Dynamixel Protocol 2.0 packets: CRC-16, byte stuffing, instruction and status packets.

What a device on the bus speaks (the emulator, :mod:`tiago_ftc.actuator.emulator`); the host side
uses ROBOTIS's ``dynamixel-sdk``. Layout (ROBOTIS e-manual, "Protocol 2.0")::

    FF FF FD 00 | ID | LEN_L LEN_H | INST | PARAM … | CRC_L CRC_H

``LEN`` counts the instruction, the (stuffed) parameters and the CRC; the CRC-16 (polynomial
0x8005, initial value 0, no reflection) covers everything before it. Inside INST … PARAM every
``FF FF FD`` is followed by an extra ``FD`` (byte stuffing), so that no header appears in a packet.
A status packet's INST is 0x55, followed by the error byte (bit 7: Alert, the device has a
hardware error; bits 0–6: the error number of :data:`ERRORS`).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "HEADER",
    "BROADCAST_ID",
    "PING",
    "READ",
    "WRITE",
    "REG_WRITE",
    "ACTION",
    "REBOOT",
    "STATUS",
    "SYNC_READ",
    "SYNC_WRITE",
    "BULK_READ",
    "BULK_WRITE",
    "ERRORS",
    "ALERT",
    "crc16",
    "stuff",
    "unstuff",
    "instruction_packet",
    "status_packet",
    "Packet",
    "PacketReader",
]

HEADER = bytes([0xFF, 0xFF, 0xFD, 0x00])
BROADCAST_ID = 0xFE

PING, READ, WRITE, REG_WRITE, ACTION = 0x01, 0x02, 0x03, 0x04, 0x05
REBOOT, STATUS = 0x08, 0x55
SYNC_READ, SYNC_WRITE, BULK_READ, BULK_WRITE = 0x82, 0x83, 0x92, 0x93

#: Status error numbers (the error byte's bits 0–6).
ERRORS = {
    0x01: "result fail",
    0x02: "instruction error",
    0x03: "CRC error",
    0x04: "data range error",
    0x05: "data length error",
    0x06: "data limit error",
    0x07: "access error",
}
#: Bit 7 of the error byte: the device has a hardware error (read Hardware Error Status, 70).
ALERT = 0x80

#: Largest packet accepted (the SDK's RXPACKET_MAX_LEN).
MAX_LENGTH = 1024


def _crc_table() -> list[int]:
    table = []
    for i in range(256):
        c = i << 8
        for _ in range(8):
            c = ((c << 1) ^ 0x8005) if c & 0x8000 else (c << 1)
        table.append(c & 0xFFFF)
    return table


_TABLE = _crc_table()


def crc16(data: bytes | bytearray) -> int:
    """CRC-16 of Protocol 2.0 (0x8005, initial 0, MSB first)."""
    crc = 0
    for b in data:
        crc = ((crc << 8) ^ _TABLE[((crc >> 8) ^ b) & 0xFF]) & 0xFFFF
    return crc


def stuff(body: bytes) -> bytes:
    """Insert ``FD`` after every ``FF FF FD`` of the instruction and parameters."""
    out = bytearray()
    for b in body:
        out.append(b)
        if len(out) >= 3 and out[-3:] == b"\xff\xff\xfd":
            out.append(0xFD)
    return bytes(out)


def unstuff(body: bytes) -> bytes:
    """Remove the ``FD`` that :func:`stuff` inserted."""
    out = bytearray()
    i = 0
    while i < len(body):
        out.append(body[i])
        if len(out) >= 3 and out[-3:] == b"\xff\xff\xfd" and i + 1 < len(body):
            if body[i + 1] == 0xFD:
                i += 1  # the stuffed byte
        i += 1
    return bytes(out)


def _packet(dxl_id: int, body: bytes) -> bytes:
    body = stuff(body)
    n = len(body) + 2
    head = HEADER + bytes([dxl_id & 0xFF, n & 0xFF, n >> 8])
    crc = crc16(head + body)
    return head + body + bytes([crc & 0xFF, crc >> 8])


def instruction_packet(dxl_id: int, instruction: int, params: bytes = b"") -> bytes:
    """An instruction packet (stuffed, with its CRC)."""
    return _packet(dxl_id, bytes([instruction]) + bytes(params))


def status_packet(dxl_id: int, error: int = 0, params: bytes = b"") -> bytes:
    """A status packet: INST 0x55, the error byte, the parameters."""
    return _packet(dxl_id, bytes([STATUS, error & 0xFF]) + bytes(params))


@dataclass(frozen=True)
class Packet:
    """One decoded packet (parameters unstuffed).

    Attributes
    ----------
    id : int
    instruction : int
    params : bytes
        For a status packet, the error byte first.
    crc_ok : bool
        False: the packet arrived whole but its CRC does not match (a device answers with a
        CRC error status when it is addressed).
    """

    id: int
    instruction: int
    params: bytes
    crc_ok: bool = True

    @property
    def error(self) -> int:
        """The error byte of a status packet."""
        return self.params[0] if self.instruction == STATUS and self.params else 0


class PacketReader:
    """Incremental decoder: :meth:`feed` bytes as they arrive, get the complete packets.

    Bytes before a header are dropped; so is a header with an impossible length.
    """

    def __init__(self) -> None:
        self._buf = bytearray()

    def feed(self, data: bytes) -> list[Packet]:
        """Append ``data``; return every packet completed by it, in order."""
        self._buf += data
        out = []
        while True:
            start = self._buf.find(HEADER)
            if start < 0:
                # keep a possible header prefix at the end
                del self._buf[: max(0, len(self._buf) - 3)]
                return out
            del self._buf[:start]
            if len(self._buf) < 7:
                return out
            n = self._buf[5] | (self._buf[6] << 8)
            if n < 3 or n > MAX_LENGTH:
                del self._buf[:1]
                continue
            end = 7 + n
            if len(self._buf) < end:
                return out
            raw = bytes(self._buf[:end])
            del self._buf[:end]
            crc = raw[-2] | (raw[-1] << 8)
            body = unstuff(raw[7:-2])
            out.append(Packet(raw[4], body[0], body[1:], crc16(raw[:-2]) == crc))
