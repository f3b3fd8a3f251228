"""Link laws: what a kind is (:mod:`.base`), one module per built-in kind
(:mod:`.kinds`), the registry that orders them (:mod:`.registry`, imported here so that
the built-ins are registered before any law is made) and the constructors from geometry
(:mod:`.contact`)."""

from granular.laws import registry  # noqa: F401  (registers the built-in kinds)
