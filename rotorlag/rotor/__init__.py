"""The rotor on its support: N blades on a hub that translates in the rotor
plane, for ground resonance (multiblade coordinates, Floquet theory).
A stage above the single-blade analyses and below the study."""
