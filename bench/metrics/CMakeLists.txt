# Image metrics (issue 4): filled in by the metrics work.
