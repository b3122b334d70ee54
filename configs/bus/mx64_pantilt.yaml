# Two MX-64(2.0) servos in current control on one Protocol 2.0 bus (docs/hardware.md).
# IDs, directions and zero offsets are how the head is assembled: find yours with
#   tiago-ftc hardware probe --port /dev/ttyUSB0
baudrate: 1000000
reply_timeout_ms: 3.0       # set the USB adapter's latency timer to 1 ms (docs/hardware.md)
startup_timeout_ms: 50.0    # per reply at start-up; the loop then waits max(reply_timeout_ms, 1.5x its round trip)
return_delay_us: 0          # Return Delay Time (9), written at start-up (default 500 µs)
model_number: 311           # MX-64(2.0)
joints:
  - name: pan
    id: 1
    direction: 1
    zero_offset: 2048        # counts at the joint's 0 rad
    current_limit_mA: 4000   # Current Limit (38): the identified map's 3 N·m
    soft_limits_deg: [-80.0, 80.0]    # 5° beyond the operating box (±75°)
  - name: tilt
    id: 2
    direction: 1
    zero_offset: 2048
    current_limit_mA: 4000
    soft_limits_deg: [-65.0, 50.0]    # 5° beyond the operating box (-60°, 45°)
safety:
  velocity_limit: 4.0       # rad/s (the operating limit is 3 rad/s)
  current_margin: 1.2
  comm_failures: 3
  retries: 2
  corrupt_window: 50
  corrupt_rate: 0.2
identified: mx64
friction_feedforward: true
feedforward_smoothing_velocity: 0.02   # rad/s, as the hardware chain of the *-hw scenarios
