# tests for dem (chanfrac_add_test(...) per file)
