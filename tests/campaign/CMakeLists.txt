# tests for campaign (chanfrac_add_test(...) per file)
