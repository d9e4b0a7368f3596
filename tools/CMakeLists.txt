# Benchmark drivers (built with the project; run by hand, never as timed tests).
