id: syn-0895
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.0633749225092149, volume: 0.03649570378244308, height: 0.7493686868686867}
- {id: 1, label: ARM_B, length: 0.15160766602986603, volume: 0.08565860572238461,
  height: 0.8621794871794871}
- {id: 2, label: LOWBODY, length: 0.06612437966894896, volume: 0.14979183275755156,
  height: 0.6369463869463868}
- {id: 3, label: UNLABELED, length: 0.015152349095802292, volume: 0.0036318540171848697,
  height: 0.755050505050505}
- {id: 4, label: HEAD, length: 0.07765653614044177, volume: 0.12729205421206483, height: 0.8863636363636362}
- {id: 5, label: LEG_B, length: 0.22483400766232356, volume: 0.24554876428381608,
  height: 0.2727272727272727}
- {id: 6, label: ARM_A, length: 0.13642791123839895, volume: 0.10319780317122862,
  height: 0.8933982683982683}
- {id: 7, label: LEG_A, length: 0.20859923590720503, volume: 0.24492869164673572,
  height: 0.2703962703962704}
- {id: 8, label: UNLABELED, length: 0.02536203871416525, volume: 0.001240145274160687,
  height: 0.9484848484848485}
- {id: 9, label: UNLABELED, length: 0.01543047651681667, volume: 0.0007972362476747275,
  height: 0.9469696969696969}
- {id: 10, label: UNLABELED, length: 0.015430476516816692, volume: 0.001417308884755071,
  height: 0.9545454545454545}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 7]
- [6, 9]
- [6, 10]
- [8, 10]
- [9, 10]
