# tests for wells (chanfrac_add_test(...) per file)
