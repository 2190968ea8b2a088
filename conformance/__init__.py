"""The conformance suite: named cases run on pygl_soft and on Mesa, compared."""
