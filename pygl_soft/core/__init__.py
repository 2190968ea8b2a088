"""GL semantics: objects, state, validation and errors. Never touches pixels."""
