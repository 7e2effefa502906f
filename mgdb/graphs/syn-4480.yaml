id: syn-4480
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 735
nodes:
- {id: 0, label: LEG_B, length: 0.11345551136865001, volume: 0.061342293443611605,
  height: 0.19230769230769237}
- {id: 1, label: LEG_A, length: 0.09286841025871446, volume: 0.10958904109589039,
  height: 0.41105769230769246}
- {id: 2, label: LEG_A, length: 0.17672836260858613, volume: 0.12561385370896871,
  height: 0.2524813895781638}
- {id: 3, label: BODY_LEGS, length: 0.12367898293013918, volume: 0.34031188076160934,
  height: 0.7024291497975711}
- {id: 4, label: ARM_B, length: 0.1796720023140243, volume: 0.10881364693719307, height: 0.7048816568047338}
- {id: 5, label: ARM_A, length: 0.18880184060011534, volume: 0.10829671749806151,
  height: 0.7335164835164837}
- {id: 6, label: HEAD, length: 0.09461572671429169, volume: 0.14474024295683638, height: 0.9278846153846155}
- {id: 7, label: UNLABELED, length: 0.0301791632054789, volume: 0.0012923235978288961,
  height: 0.4846153846153847}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
