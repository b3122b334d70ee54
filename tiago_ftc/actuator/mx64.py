"""The MX-64(2.0) control table (ROBOTIS e-manual) and one servo's register memory.

Only the entries a current-controlled head uses are modelled; a READ or WRITE elsewhere in the
table is answered as the servo does for an address it has (zeros) unless it is past the table's
end (data range error). EEPROM entries (addresses below 64) can be written only with the torque
off (access error otherwise); read-only entries refuse writes (access error); a value outside an
entry's range is a data range error (Protocol 2.0 status errors).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "MODEL_NUMBER",
    "ENTRIES",
    "Entry",
    "ServoMemory",
    "CURRENT_UNIT_MA",
    "VELOCITY_UNIT_RPM",
    "COUNTS_PER_REV",
    "TABLE_SIZE",
]

#: MX-64(2.0)'s model number (address 0).
MODEL_NUMBER = 311
#: Goal / Present Current unit, mA.
CURRENT_UNIT_MA = 3.36
#: Present Velocity unit, rev/min.
VELOCITY_UNIT_RPM = 0.229
#: Present Position counts per revolution (0.088° each).
COUNTS_PER_REV = 4096
#: Control table size, bytes (EEPROM 0–63, RAM 64–146 and the indirect area up to 661).
TABLE_SIZE = 662


@dataclass(frozen=True)
class Entry:
    """One control-table entry: address, size (bytes), access, range, initial value."""

    name: str
    address: int
    size: int
    access: str  # "R" or "RW"
    eeprom: bool
    low: int
    high: int
    initial: int = 0
    signed: bool = False


def _e(name, address, size, access, low, high, initial=0, signed=False):
    return Entry(name, address, size, access, address < 64, low, high, initial, signed)


#: The entries modelled (e-manual, MX-64(2.0) control table).
ENTRIES = {
    e.name: e
    for e in (
        _e("model_number", 0, 2, "R", 0, 65535, MODEL_NUMBER),
        _e("firmware_version", 6, 1, "R", 0, 255, 45),
        _e("id", 7, 1, "RW", 0, 252, 1),
        _e("baud_rate", 8, 1, "RW", 0, 7, 1),
        _e("return_delay_time", 9, 1, "RW", 0, 254, 250),
        _e("drive_mode", 10, 1, "RW", 0, 5, 0),
        _e("operating_mode", 11, 1, "RW", 0, 16, 3),
        _e("homing_offset", 20, 4, "RW", -1044479, 1044479, 0, True),
        _e("temperature_limit", 31, 1, "RW", 0, 100, 80),
        _e("current_limit", 38, 2, "RW", 0, 1941, 1941),
        _e("velocity_limit", 44, 4, "RW", 0, 1023, 285),
        _e("max_position_limit", 48, 4, "RW", 0, 4095, 4095),
        _e("min_position_limit", 52, 4, "RW", 0, 4095, 0),
        _e("shutdown", 63, 1, "RW", 0, 255, 52),
        _e("torque_enable", 64, 1, "RW", 0, 1, 0),
        _e("led", 65, 1, "RW", 0, 1, 0),
        _e("status_return_level", 68, 1, "RW", 0, 2, 2),
        _e("hardware_error_status", 70, 1, "R", 0, 255, 0),
        _e("goal_pwm", 100, 2, "RW", -885, 885, 0, True),
        _e("goal_current", 102, 2, "RW", -1941, 1941, 0, True),
        _e("goal_velocity", 104, 4, "RW", -1023, 1023, 0, True),
        _e("goal_position", 116, 4, "RW", 0, 4095, 0, True),
        _e("realtime_tick", 120, 2, "R", 0, 32767, 0),
        _e("moving", 122, 1, "R", 0, 1, 0),
        _e("present_pwm", 124, 2, "R", -885, 885, 0, True),
        _e("present_current", 126, 2, "R", -32768, 32767, 0, True),
        _e("present_velocity", 128, 4, "R", -(2**31), 2**31 - 1, 0, True),
        _e("present_position", 132, 4, "R", -(2**31), 2**31 - 1, 0, True),
        _e("present_input_voltage", 144, 2, "R", 0, 300, 120),
        _e("present_temperature", 146, 1, "R", 0, 100, 30),
    )
}
_BY_ADDRESS = {e.address: e for e in ENTRIES.values()}


class ServoMemory:
    """One servo's control table as bytes, with the access rules of the e-manual.

    Parameters
    ----------
    dxl_id : int
    """

    def __init__(self, dxl_id: int):
        self.data = bytearray(TABLE_SIZE)
        for e in ENTRIES.values():
            self._put(e, e.initial)
        self._put(ENTRIES["id"], dxl_id)

    def _put(self, e: Entry, value: int) -> None:
        self.data[e.address : e.address + e.size] = int(value).to_bytes(
            e.size, "little", signed=e.signed
        )

    def get(self, name: str) -> int:
        """An entry's value (signed where the entry is)."""
        e = ENTRIES[name]
        return int.from_bytes(self.data[e.address : e.address + e.size], "little", signed=e.signed)

    def set(self, name: str, value: int) -> None:
        """Set an entry from the device's side (present values, error status), clipped."""
        e = ENTRIES[name]
        self._put(e, max(e.low, min(e.high, int(value))))

    def read(self, address: int, length: int) -> tuple[int, bytes]:
        """``(error, data)`` of a READ: data range error past the table's end."""
        if length < 1 or address < 0 or address + length > TABLE_SIZE:
            return 0x04, b""
        return 0, bytes(self.data[address : address + length])

    def write(self, address: int, data: bytes) -> int:
        """Apply a WRITE; the status error (0: done). Nothing is written on an error."""
        if not data or address < 0 or address + len(data) > TABLE_SIZE:
            return 0x04
        torque_on = self.get("torque_enable") == 1
        changes = []
        a = address
        while a < address + len(data):
            e = _BY_ADDRESS.get(a)
            if e is None:
                a += 1  # an address the model does not use: accepted, kept as bytes
                continue
            if a + e.size > address + len(data):
                return 0x05  # a partial entry: data length error
            if e.access == "R" or (e.eeprom and torque_on):
                return 0x07
            chunk = data[a - address : a - address + e.size]
            value = int.from_bytes(chunk, "little", signed=e.signed)
            if not e.low <= value <= e.high:
                return 0x04
            if e.name == "goal_current" and abs(value) > self.get("current_limit"):
                return 0x04  # beyond Current Limit (38): data range error
            changes.append((e, value))
            a += e.size
        # bytes at addresses no entry covers are written as they are
        self.data[address : address + len(data)] = data
        for e, value in changes:
            self._put(e, value)
        return 0
