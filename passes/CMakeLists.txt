# Passes are added here as they land (one folder each).
