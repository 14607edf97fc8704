"""perception: observations to labelled 3-D objects with geometry, and candidate verification."""
