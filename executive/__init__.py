"""errand's executive: protocols, messages, the sim clock, the tick runner and the CLI."""
