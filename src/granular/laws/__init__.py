"""Link laws: the registry of link kinds and the constructors that turn geometry and
elastic constants into a kind and its per-link parameters."""
