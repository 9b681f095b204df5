local g = param("glued", false)
