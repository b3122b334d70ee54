"""Dynamixel MX-64 actuator: model, identification, compensation, test bench (thesis ch. 8)."""
