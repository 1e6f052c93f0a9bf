# Tools are added here as they land.
