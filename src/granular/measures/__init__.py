"""Wave measures (speeds, widths, humps), each defined once for every chapter."""
