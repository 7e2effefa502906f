id: syn-4690
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1725
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1725
nodes:
- {id: 0, label: LEG_B, length: 0.2478042508392541, volume: 0.2477119733756902, height: 0.26699588477366254}
- {id: 1, label: LEG_A, length: 0.232847175041987, volume: 0.2326601618637017, height: 0.26680384087791503}
- {id: 2, label: BODY, length: 0.08063904792706462, volume: 0.19075712881022616, height: 0.6669087388041638}
- {id: 3, label: HEAD_UPARM, length: 0.26049499492437217, volume: 0.23167687769457682,
  height: 0.8899176954732511}
- {id: 4, label: ARM_A, length: 0.17821453126732215, volume: 0.09719385825580515,
  height: 0.7867564534231202}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
