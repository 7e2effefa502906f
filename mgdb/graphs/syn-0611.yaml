id: syn-0611
topology: ARM_C+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_C, length: 0.3684545298126916, volume: 0.19495194846340688, height: 0.7939117199391172}
- {id: 1, label: LOWBODY, length: 0.05878632216630653, volume: 0.04372161791107826,
  height: 0.6864535768645359}
- {id: 2, label: BODY, length: 0.05626478758638904, volume: 0.027246805364874855,
  height: 0.8538812785388128}
- {id: 3, label: BODY_LEGS, length: 0.3588305898161103, volume: 0.5663744851621079,
  height: 0.32954251744636853}
- {id: 4, label: LOWBODY, length: 0.053743253006471495, volume: 0.05206463195691202,
  height: 0.7345890410958903}
- {id: 5, label: UNLABELED, length: 0.0207841035224062, volume: 0.006230858591192312,
  height: 0.817351598173516}
- {id: 6, label: HEAD, length: 0.08313641408962477, volume: 0.10940965255042771, height: 0.9178082191780823}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [5, 6]
