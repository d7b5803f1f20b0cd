"""tomcli: a Theory-of-Mind engine that tracks beliefs about beliefs with Dynamic Epistemic Logic."""

__version__ = "0.1.0"
