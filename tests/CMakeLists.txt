# Whole-program tests: the CLI as a user runs it, and an installed-package consumer.
