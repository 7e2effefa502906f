id: syn-2730
topology: ARM_C+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_C, length: 0.42853651247281177, volume: 0.18885085574572127,
  height: 0.7968143761486624}
- {id: 1, label: LOWBODY, length: 0.07717491832822918, volume: 0.03374083129584352,
  height: 0.6987951807228916}
- {id: 2, label: BODY_LEGS, length: 0.34842304121807344, volume: 0.5948166259168703,
  height: 0.32141469102215314}
- {id: 3, label: BODY, length: 0.050328753749622535, volume: 0.06777506112469438,
  height: 0.7362784471218206}
- {id: 4, label: HEAD, length: 0.09553677423126315, volume: 0.11481662591687042, height: 0.9029057406094968}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
