# bench/: Google Benchmark programs (figures, never pass/fail).
