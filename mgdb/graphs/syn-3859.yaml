id: syn-3859
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 630
nodes:
- {id: 0, label: LOWBODY, length: 0.018643524525234167, volume: 0.05131631698516637,
  height: 0.6807692307692308}
- {id: 1, label: LEG_A, length: 0.24037078673381354, volume: 0.2519043164506214, height: 0.3400313971742543}
- {id: 2, label: LEG_B, length: 0.16703258137223, volume: 0.18441801416544165, height: 0.4167832167832167}
- {id: 3, label: LOWBODY, length: 0.08444828207438132, volume: 0.02859815581985834,
  height: 0.5461538461538461}
- {id: 4, label: LOWBODY, length: 0.05998700022307753, volume: 0.14887077375384203,
  height: 0.7552447552447553}
- {id: 5, label: BODY, length: 0.014467202807553273, volume: 0.015501804089269008,
  height: 0.8153846153846154}
- {id: 6, label: ARM_A, length: 0.16215391473939172, volume: 0.10650808499265, height: 0.7379310344827585}
- {id: 7, label: ARM_B, length: 0.16551104083414722, volume: 0.08566083121742615,
  height: 0.7249999999999999}
- {id: 8, label: HEAD, length: 0.0873856666901712, volume: 0.12722170252572496, height: 0.9028846153846154}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 4]
- [2, 3]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
