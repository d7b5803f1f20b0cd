"""Where answers go: the registered sinks, and the voice that says each reply through all of them."""
