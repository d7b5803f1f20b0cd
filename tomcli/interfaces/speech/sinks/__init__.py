"""The sinks, one module each: a module here that registers a sink (`registry.sink`) is all a new
sink needs; `registry.sink_kinds` imports every module of this package."""
