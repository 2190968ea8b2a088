"""Object names, allocated as Mesa 22.3 allocates them.

Mesa keeps each namespace in a hash table and hands out ``MaxKey + 1``
onwards (``_mesa_HashFindFreeKeyBlock``, ``src/mesa/main/hash.c``); MaxKey
never goes down, so deleted names are not reused, and binding an unused name
(which creates the object) moves MaxKey too. Measured: glGenTextures(5),
delete 2 and 4, glGenTextures(3) gives 6, 7, 8; binding 100 then generating
gives 101, 102.
"""
from __future__ import annotations


class NameTable:
    """A namespace of GL objects keyed by name."""

    def __init__(self):
        self.objects: dict[int, object] = {}
        self.max_key = 0

    def allocate(self, count: int) -> list[int]:
        """Reserve ``count`` consecutive fresh names and return them."""
        first = self.max_key + 1
        self.max_key += count
        return list(range(first, first + count))

    def insert(self, name: int, obj) -> None:
        """Store ``obj`` under ``name``."""
        self.objects[name] = obj
        self.max_key = max(self.max_key, name)

    def get(self, name: int):
        """Return the object called ``name`` or ``None``."""
        return self.objects.get(name)

    def remove(self, name: int) -> None:
        """Forget ``name`` (it is not handed out again)."""
        self.objects.pop(name, None)
