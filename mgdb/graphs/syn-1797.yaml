id: syn-1797
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1789856389322368, volume: 0.10529839326702373, height: 0.8299120234604105}
- {id: 1, label: LEG_B, length: 0.21691325953289492, volume: 0.23718439173680184,
  height: 0.250097125097125}
- {id: 2, label: BODY, length: 0.08165998466067133, volume: 0.19672915072685537, height: 0.5684046345811052}
- {id: 3, label: HEAD, length: 0.07660367406948136, volume: 0.11620122417750574, height: 0.7663352272727272}
- {id: 4, label: LEG_A, length: 0.26726631249514576, volume: 0.2408186687069625, height: 0.2191328175370728}
- {id: 5, label: ARM_A, length: 0.17857113030956992, volume: 0.10376817138485081,
  height: 0.8299120234604105}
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
