"""Epistemic planning: what the robot should say, to whom, to make a goal true (`tom plan`).

`goals` reads a goal as yes/no questions on a story, `steps` lists what the robot can do next
as sentences of the story language, and `search` finds the cheapest sequence of them by
uniform-cost search over the engine's own states, bisimilar states merged, each plan replayed
from the story's text before it is given.  Section 6.3's helpful announcement is the one-step case.
"""
