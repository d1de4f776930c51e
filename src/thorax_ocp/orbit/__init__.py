"""One periodic orbit: collocation, event meshes, starting guesses, the periodic Newton method and
IPOPT, shooting on the CVODES cycle map, CVODES verification and Floquet multipliers, start-up from
rest."""
