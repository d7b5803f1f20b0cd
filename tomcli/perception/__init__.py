"""The perception bridge: a robot's world model (frames, events) turned into belief updates."""
