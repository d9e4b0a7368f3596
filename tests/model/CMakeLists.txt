# tests for model (chanfrac_add_test(...) per file)
