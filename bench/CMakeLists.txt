# Benchmarks write JSON reports (see bench/README.md); they are never timed
# unit tests.
