id: syn-0223
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24487465998198024, volume: 0.11461644575061476,
  height: 0.8423694779116464}
- {id: 1, label: BODY_LEGS, length: 0.39184218691745726, volume: 0.6514124632639597,
  height: 0.3573706591070163}
- {id: 2, label: HEAD, length: 0.11840849311858224, volume: 0.12061416661668564, height: 0.8909321496512366}
- {id: 3, label: ARM_A, length: 0.24487465998198027, volume: 0.11335692436873988,
  height: 0.8423694779116464}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
