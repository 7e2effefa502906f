id: syn-0939
topology: ARM+BODY+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: full~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 2
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.06049072812657811, volume: 0.012550465157100229,
  height: 0.5920709441836203}
- {id: 1, label: ARM_A, length: 0.12490369771968418, volume: 0.11137440758293839,
  height: 0.7442879499217527}
- {id: 2, label: BODY, length: 0.09398563225171465, volume: 0.07740916271721959, height: 0.6021126760563381}
- {id: 3, label: LEG_B, length: 0.20380746317941628, volume: 0.10356327891872917,
  height: 0.1647887323943662}
- {id: 4, label: LEG_A, length: 0.1938729889579901, volume: 0.09662980516061086, height: 0.17957746478873232}
- {id: 5, label: BODY_LEGS, length: 0.09866625583747397, volume: 0.18465859224153064,
  height: 0.46541471048513294}
- {id: 6, label: HEAD_UPARM, length: 0.12315315901064554, volume: 0.1720203615938213,
  height: 0.8930620761606677}
- {id: 7, label: BODY_ARM, length: 0.10112007491649712, volume: 0.24179392662804985,
  height: 0.6690140845070423}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 7]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 7]
- [6, 7]
