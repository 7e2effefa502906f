id: syn-3352
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.25962625888562185, volume: 0.25476726282127204,
  height: 0.2344919786096256}
- {id: 1, label: LOWBODY, length: 0.07401111957763033, volume: 0.16279758379722845,
  height: 0.5590686274509804}
- {id: 2, label: LEG_A, length: 0.24146500274754337, volume: 0.2320857515101267, height: 0.24444444444444444}
- {id: 3, label: ARM_B, length: 0.14818453934002263, volume: 0.08142840222669666,
  height: 0.8586666666666667}
- {id: 4, label: BODY, length: 0.028931196676216374, volume: 0.03991472225512258,
  height: 0.6823529411764704}
- {id: 5, label: HEAD, length: 0.07257765844298744, volume: 0.1178491057680919, height: 0.7938375350140057}
- {id: 6, label: ARM_A, length: 0.17520422432997804, volume: 0.11115717162146156,
  height: 0.7693864642631247}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
