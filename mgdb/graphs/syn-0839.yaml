id: syn-0839
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
nodes:
- {id: 0, label: ARM_A, length: 0.18321917609508806, volume: 0.1210010624483532, height: 0.8143306705398209}
- {id: 1, label: LEG_B, length: 0.26716302260428654, volume: 0.2428874985243773, height: 0.27416724901001627}
- {id: 2, label: BODY, length: 0.08406722931789644, volume: 0.19295242592373982, height: 0.6917912064110895}
- {id: 3, label: LEG_A, length: 0.26045638401215265, volume: 0.23403376224766853,
  height: 0.27416724901001627}
- {id: 4, label: HEAD_UPARM, length: 0.2050941879705763, volume: 0.20912525085586117,
  height: 0.9492798353909466}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
