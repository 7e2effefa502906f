id: syn-1760
topology: ARM+ARM_C+BODY+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.0500937448414949, volume: 0.09208119970738844, height: 0.8080808080808081}
- {id: 1, label: ARM_C, length: 0.1538441263358296, volume: 0.1163130943672275, height: 0.7174025974025973}
- {id: 2, label: LEG_B, length: 0.2918732245510306, volume: 0.23491221653255306, height: 0.26969696969696966}
- {id: 3, label: LOWARM_A, length: 0.04367983001338815, volume: 0.05897951719092904,
  height: 0.7337662337662337}
- {id: 4, label: HEAD_UPARM, length: 0.11798540196733995, volume: 0.19019751280175567,
  height: 0.8954203691045796}
- {id: 5, label: BODY, length: 0.046061789424552635, volume: 0.07507315288953914,
  height: 0.6354016354016353}
- {id: 6, label: LEG_A, length: 0.2964618828663641, volume: 0.23244330651060718, height: 0.269570707070707}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [5, 6]
