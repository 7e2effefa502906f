id: syn-4519
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1635
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1635
nodes:
- {id: 0, label: ARM_B, length: 0.20604780520263377, volume: 0.11362115127175368,
  height: 0.8099358974358973}
- {id: 1, label: BODY, length: 0.01904716916664667, volume: 0.01623159303882195, height: 0.6923076923076922}
- {id: 2, label: HEAD, length: 0.08171354492254373, volume: 0.11546184738955823, height: 0.8145956607495068}
- {id: 3, label: BODY_LEGS, length: 0.13492095494489642, volume: 0.34111445783132527,
  height: 0.49810479375696753}
- {id: 4, label: LEG_B, length: 0.19594744666632835, volume: 0.15704484605087016,
  height: 0.236604774535809}
- {id: 5, label: LEG_A, length: 0.2058754408463198, volume: 0.1625669344042838, height: 0.22983682983682982}
- {id: 6, label: ARM_A, length: 0.1564476382506312, volume: 0.09395917001338687, height: 0.8239316239316238}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
