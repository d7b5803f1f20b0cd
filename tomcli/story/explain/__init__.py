"""Why an answer is what it is: the events each point of view saw and missed, engine by engine."""
