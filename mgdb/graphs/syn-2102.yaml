id: syn-2102
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.043655899652346716, volume: 0.0348750743604997,
  height: 0.7532467532467533}
- {id: 1, label: ARM_B, length: 0.16004529075813803, volume: 0.13741820345032718,
  height: 0.7235023041474654}
- {id: 2, label: BODY, length: 0.01809084129291611, volume: 0.011600237953599046,
  height: 0.7792207792207791}
- {id: 3, label: LEG_B, length: 0.19575122437693468, volume: 0.1945270672218917, height: 0.25550536420101627}
- {id: 4, label: UNLABELED, length: 0.011375491339383495, volume: 0.007882212968471147,
  height: 0.5584415584415584}
- {id: 5, label: LOWBODY, length: 0.05737175033535534, volume: 0.10983045806067816,
  height: 0.6632034632034631}
- {id: 6, label: HEAD, length: 0.082143984992053, volume: 0.1299077929803688, height: 0.894736842105263}
- {id: 7, label: UNLABELED, length: 0.011375491339383495, volume: 0.006989886972040452,
  height: 0.5584415584415584}
- {id: 8, label: LOWBODY, length: 0.01809084129291611, volume: 0.010930993456276026,
  height: 0.7792207792207791}
- {id: 9, label: LEG_A, length: 0.19575122437693468, volume: 0.19445270672218917,
  height: 0.25550536420101627}
- {id: 10, label: ARM_A, length: 0.16269206059129165, volume: 0.12931290898274836,
  height: 0.7235023041474654}
- {id: 11, label: LOWBODY, length: 0.04365589965234671, volume: 0.03227245687091017,
  height: 0.7532467532467533}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 9]
- [7, 10]
- [8, 10]
- [8, 11]
- [9, 10]
- [10, 11]
