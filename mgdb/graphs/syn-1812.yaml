id: syn-1812
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
nodes:
- {id: 0, label: BODY, length: 0.08629603439605715, volume: 0.19489172681843417, height: 0.6754519989814107}
- {id: 1, label: LEG_B, length: 0.24428382780218716, volume: 0.22681843420322043,
  height: 0.26158238924196364}
- {id: 2, label: ARM_B, length: 0.1508311981031422, volume: 0.10568202850268368, height: 0.6970529470529471}
- {id: 3, label: HEAD, length: 0.08291542560512488, volume: 0.12530075883768274, height: 0.8957219251336896}
- {id: 4, label: LEG_A, length: 0.25563397810397726, volume: 0.2499537294095872, height: 0.2677669552669552}
- {id: 5, label: ARM_A, length: 0.18003953598951147, volume: 0.09735332222839163,
  height: 0.6824269480519479}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 5]
