# tests for report (chanfrac_add_test(...) per file)
