"""stochgram: stochastic empirical observability Gramians."""
