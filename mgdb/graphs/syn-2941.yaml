id: syn-2941
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: pose
  name: hands_clasped
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
nodes:
- {id: 0, label: ARM_C, length: 0.2858504837096364, volume: 0.19409892970783918, height: 0.7959839357429719}
- {id: 1, label: LEG_B, length: 0.23244454125335165, volume: 0.2382846398611513, height: 0.2673334848829279}
- {id: 2, label: LOWBODY, length: 0.04945908953396365, volume: 0.04194388197859416,
  height: 0.6997991967871487}
- {id: 3, label: LOWBODY, length: 0.047891763439228206, volume: 0.1090540931443448,
  height: 0.6325301204819276}
- {id: 4, label: BODY, length: 0.04408308374723394, volume: 0.026612669945039052,
  height: 0.8497991967871484}
- {id: 5, label: LOWBODY, length: 0.04382435838856202, volume: 0.05749204512583165,
  height: 0.7546184738955825}
- {id: 6, label: HEAD, length: 0.06400213867467254, volume: 0.10312409603702632, height: 0.9255689424364123}
- {id: 7, label: LEG_A, length: 0.2324445412533516, volume: 0.22938964420017355, height: 0.26710616049102065}
edges:
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 3]
- [1, 7]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
