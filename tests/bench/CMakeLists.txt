# Benchmarks: built, never run by CTest by default.
