local sim = bilayer.new(5)
