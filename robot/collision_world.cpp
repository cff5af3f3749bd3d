// Placeholder: filled in by the robot issue's work in progress.
