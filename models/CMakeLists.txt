# The bundled MJCF models are data; the generator that writes them lives in
# models/generator (added with the fish models).
