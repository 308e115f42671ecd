"""Tools for property tests: Hypothesis strategies (rcac.testing.strategies)."""
