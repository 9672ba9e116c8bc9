"""Planning, before any scene exists: a PackSpec -> what to build.

* :mod:`.population`: every grain's shape, size, layer, group and the container it goes into;
* :mod:`.presets`: the solver options (timestep, iterations, contact softness) for those grains.
"""
