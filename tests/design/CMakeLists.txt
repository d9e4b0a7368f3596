# tests for design (chanfrac_add_test(...) per file)
