id: syn-2247
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19723497673329543, volume: 0.10859341598973919,
  height: 0.7521112767014406}
- {id: 1, label: BODY, length: 0.06475430920808024, volume: 0.13303406013966082, height: 0.5914249684741488}
- {id: 2, label: LEG_B, length: 0.22524193492664052, volume: 0.274903805044891, height: 0.2812105926860025}
- {id: 3, label: HEAD, length: 0.09965303531037766, volume: 0.12320079806184979, height: 0.859744990892532}
- {id: 4, label: ARM_A, length: 0.1972349767332954, volume: 0.10816588285592132, height: 0.7521112767014406}
- {id: 5, label: LEG_A, length: 0.21588076708831055, volume: 0.2521020379079379, height: 0.26821493624772313}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
