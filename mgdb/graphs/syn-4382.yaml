id: syn-4382
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1080
nodes:
- {id: 0, label: ARM_A, length: 0.1705225371120013, volume: 0.1102030392031669, height: 0.604121863799283}
- {id: 1, label: HEAD, length: 0.08284053140181391, volume: 0.10547822755714469, height: 0.7577284946236559}
- {id: 2, label: BODY_LEGS, length: 0.1405819480231469, volume: 0.37875111735410544,
  height: 0.5268153458117617}
- {id: 3, label: LEG_A, length: 0.20911035002436174, volume: 0.1525986464053122, height: 0.16531165311653118}
- {id: 4, label: ARM_B, length: 0.1935412751525747, volume: 0.09705018516153749, height: 0.8385362469649671}
- {id: 5, label: LEG_B, length: 0.2034033582861015, volume: 0.15591878431873327, height: 0.17892850405583857}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
