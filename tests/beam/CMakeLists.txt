# Filled by the beam work (issue 3).
