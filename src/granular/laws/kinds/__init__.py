"""The built-in link kinds, one module each (a kind's law, its inverses, its scene
entry and its constructor). :mod:`granular.laws.registry` registers them in the order
of :data:`granular.laws.registry.BUILTIN`."""
