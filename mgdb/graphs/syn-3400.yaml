id: syn-3400
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16749611028250685, volume: 0.11004093426438719,
  height: 0.737037037037037}
- {id: 1, label: LEG_B, length: 0.22907820216319205, volume: 0.23952564411268965,
  height: 0.27858293075684387}
- {id: 2, label: BODY, length: 0.07413831006109037, volume: 0.1718637129785697, height: 0.6489197530864198}
- {id: 3, label: HEAD, length: 0.09956670763551828, volume: 0.12834095834336623, height: 0.8820987654320988}
- {id: 4, label: LEG_A, length: 0.2434495806850971, volume: 0.2400072236937154, height: 0.2505446623093681}
- {id: 5, label: ARM_A, length: 0.18627108917259563, volume: 0.11022152660727186,
  height: 0.7216610549943883}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
