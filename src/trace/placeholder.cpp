// placeholder until the ray tracer lands
