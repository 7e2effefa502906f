id: syn-2255
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1910927987770137, volume: 0.11153665780834768, height: 0.6104166666666666}
- {id: 1, label: BODY, length: 0.07813693917629018, volume: 0.1510082851336564, height: 0.5716931216931217}
- {id: 2, label: UNLABELED, length: 0.011999121724963334, volume: 0.005236829763951853,
  height: 0.6555555555555556}
- {id: 3, label: HEAD, length: 0.09219144231705206, volume: 0.12771611692981086, height: 0.7555555555555554}
- {id: 4, label: LEG_B, length: 0.23171152255331323, volume: 0.24566202907612944,
  height: 0.23412135539795106}
- {id: 5, label: ARM_A, length: 0.18104812631119874, volume: 0.11356886040331406,
  height: 0.8333333333333331}
- {id: 6, label: LEG_A, length: 0.2138200491401688, volume: 0.24527122088478975, height: 0.4056481481481481}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
