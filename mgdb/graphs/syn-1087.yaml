id: syn-1087
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+kick_r+rest+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: kick_r
  left_arm_pose: rest
  right_arm_pose: walk_r
nodes:
- {id: 0, label: UNLABELED, length: 0.01984178733850681, volume: 0.003486750348675035,
  height: 0.5270270270270271}
- {id: 1, label: ARM_B, length: 0.14674472461595392, volume: 0.1044281729428173, height: 0.7010135135135135}
- {id: 2, label: UNLABELED, length: 0.020499242280951676, volume: 0.000610181311018131,
  height: 0.5337837837837838}
- {id: 3, label: LEG_B, length: 0.2181044613175073, volume: 0.2336122733612273, height: 0.41078578578578584}
- {id: 4, label: BODY, length: 0.07664139306794439, volume: 0.1763423988842399, height: 0.6759759759759758}
- {id: 5, label: HEAD, length: 0.09171665000940811, volume: 0.1249128312412831, height: 0.897804054054054}
- {id: 6, label: ARM_A, length: 0.18403473048150992, volume: 0.10608437935843792,
  height: 0.738899613899614}
- {id: 7, label: LEG_A, length: 0.24241701088821785, volume: 0.25052301255230125,
  height: 0.27187187187187173}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
