id: syn-4311
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_A, length: 0.14129509308805163, volume: 0.08697813121272366,
  height: 0.6763191763191763}
- {id: 1, label: HEAD_UPARM, length: 0.11923552926025431, volume: 0.15531809145129225,
  height: 0.8843843843843843}
- {id: 2, label: ARM_B, length: 0.134143922075843, volume: 0.10760437375745527, height: 0.7275960170697011}
- {id: 3, label: BODY_LEGS, length: 0.1376295349721688, volume: 0.3154821073558648,
  height: 0.6087516087516087}
- {id: 4, label: LEG_A, length: 0.23570883357092093, volume: 0.16190357852882703,
  height: 0.22475106685632995}
- {id: 5, label: LEG_B, length: 0.23198708703276136, volume: 0.17271371769383698,
  height: 0.22475106685632995}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
