id: syn-4195
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 510
nodes:
- {id: 0, label: LEG_A, length: 0.18054920740922167, volume: 0.13255139361836296,
  height: 0.21970357454228417}
- {id: 1, label: BODY_LEGS, length: 0.15609467117982714, volume: 0.42149073023079836,
  height: 0.6013513513513513}
- {id: 2, label: LEG_B, length: 0.1902218725022676, volume: 0.1415058645478623, height: 0.19833068362480127}
- {id: 3, label: ARM_A, length: 0.17898493733556578, volume: 0.10430066843233701,
  height: 0.7907585004359197}
- {id: 4, label: HEAD, length: 0.0798752460974395, volume: 0.10568798082986507, height: 0.9115186615186616}
- {id: 5, label: UNLABELED, length: 0.016846084387218088, volume: 0.008702232311766932,
  height: 0.7987987987987987}
- {id: 6, label: ARM_B, length: 0.17085761915737063, volume: 0.08500441417581032,
  height: 0.7375259875259875}
- {id: 7, label: UNLABELED, length: 0.02657036193108958, volume: 0.0007567158531971245,
  height: 0.5686936936936936}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
