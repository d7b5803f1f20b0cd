"""The general engine: edge-conditioned observability on plausibility models, regression past the bound."""
