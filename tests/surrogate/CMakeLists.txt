# tests for surrogate (chanfrac_add_test(...) per file)
