id: syn-1869
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_C, length: 0.2977919040500513, volume: 0.20221125730994152, height: 0.7928540305010893}
- {id: 1, label: LEG_B, length: 0.20549200072968904, volume: 0.22724780701754385,
  height: 0.2934472934472933}
- {id: 2, label: LOWBODY, length: 0.04749560554160497, volume: 0.04504751461988304,
  height: 0.6945454545454548}
- {id: 3, label: BODY, length: 0.04915658386381342, volume: 0.028782894736842105,
  height: 0.8457777777777779}
- {id: 4, label: LOWBODY, length: 0.03622982419114599, volume: 0.050804093567251456,
  height: 0.7422222222222222}
- {id: 5, label: HEAD, length: 0.061467927374225295, volume: 0.10407529239766082,
  height: 0.9117460317460316}
- {id: 6, label: LOWBODY, length: 0.04917236886013112, volume: 0.11083698830409355,
  height: 0.6258585858585858}
- {id: 7, label: LEG_A, length: 0.25319378538933895, volume: 0.2309941520467836, height: 0.25711583924349873}
edges:
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 6]
- [1, 7]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
