"""Pixel formats: client formats and types, internal formats, and conversion.

``client``   the application side: (format, type) pairs, their legality,
             their byte layout, raw decode and encode.
``internal`` the server side: each internal format, the format Mesa stores it
             in on llvmpipe, and conversion between client values and stored
             texels, as Mesa's texstore and pack code convert.
"""
