id: syn-4496
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3615
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3615
nodes:
- {id: 0, label: LEG_B, length: 0.21557178064300664, volume: 0.20995222212205894,
  height: 0.22621951219512193}
- {id: 1, label: LOWBODY, length: 0.08915919666484196, volume: 0.23979085910033354,
  height: 0.5692708333333334}
- {id: 2, label: LEG_A, length: 0.22993247078249837, volume: 0.20706752005769405,
  height: 0.23156249999999995}
- {id: 3, label: ARM_B, length: 0.1916256719619815, volume: 0.10655368250247903, height: 0.8256510416666667}
- {id: 4, label: BODY, length: 0.014504029839376669, volume: 0.011178220499414046,
  height: 0.6861111111111111}
- {id: 5, label: HEAD, length: 0.09711887242893656, volume: 0.12990173983593256, height: 0.8055555555555556}
- {id: 6, label: ARM_A, length: 0.16208797767935842, volume: 0.0955557558820878, height: 0.8365384615384615}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
