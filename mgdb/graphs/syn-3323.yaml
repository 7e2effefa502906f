id: syn-3323
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.052723011183037745, volume: 0.0018960715767020204,
  height: 0.9798313164649798}
- {id: 1, label: UNLABELED, length: 0.032886651476667056, volume: 0.0021923327605617112,
  height: 0.951045104510451}
- {id: 2, label: ARM_A, length: 0.17317650163731313, volume: 0.10262487408899686,
  height: 0.7875412541254125}
- {id: 3, label: LEG_B, length: 0.23384598694855932, volume: 0.215500385139539, height: 0.20024247322691455}
- {id: 4, label: BODY, length: 0.09280964376019536, volume: 0.24530426023582388, height: 0.5346534653465347}
- {id: 5, label: LEG_A, length: 0.22310105078679207, volume: 0.21958878947680274,
  height: 0.20024247322691455}
- {id: 6, label: HEAD_UPARM, length: 0.19145715420743528, volume: 0.21289328672157373,
  height: 0.7872625100347871}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
