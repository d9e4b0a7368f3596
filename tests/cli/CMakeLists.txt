# tests for cli (chanfrac_add_test(...) per file)
