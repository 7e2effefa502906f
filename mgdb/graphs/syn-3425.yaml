id: syn-3425
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16060363557808302, volume: 0.10251033840060574,
  height: 0.6788533444121313}
- {id: 1, label: LEG_B, length: 0.2513933500956042, volume: 0.22459083231405438, height: 0.2621254247760272}
- {id: 2, label: BODY, length: 0.07633831701484935, volume: 0.1712388607373755, height: 0.668925702811245}
- {id: 3, label: HEAD, length: 0.0950687091519352, volume: 0.14392218533403225, height: 0.8909321496512366}
- {id: 4, label: LEG_A, length: 0.25599235258144526, volume: 0.24689847981827712,
  height: 0.2676365840721376}
- {id: 5, label: ARM_A, length: 0.1606036355780829, volume: 0.11083930339565495, height: 0.7095970087245533}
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
