"""Built-in assets: default scenes (TOML) and example meshes (installed as particula_mj.assets)."""
