"""seakeep: ship seakeeping by strip theory, exposed as an FMI co-simulation unit.

Conventions (one set everywhere; see DESIGN.md): SI units; body axes x forward, y to
starboard, z down; heave positive down, roll starboard-down, pitch bow-up, yaw
bow-to-starboard; wave elevation positive up; heading mu = 180 deg head seas.
"""

__version__ = "0.1.0"
