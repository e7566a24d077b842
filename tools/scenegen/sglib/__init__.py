"""scenegen library: mesh builders, a deterministic glTF writer and LAMPA_fixed_function helpers."""
