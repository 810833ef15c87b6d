# Filled by the plate work (issue 4).
