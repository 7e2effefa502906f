id: syn-4524
topology: ARM+BODY_LEGS+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2535
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2535
nodes:
- {id: 0, label: LOWARM_A, length: 0.10072331421673149, volume: 0.08065630397236614,
  height: 0.6588388780169602}
- {id: 1, label: BODY_UPARM, length: 0.06496473935394789, volume: 0.09395509499136442,
  height: 0.7387113140537799}
- {id: 2, label: BODY_LEGS, length: 0.1316675456199332, volume: 0.2729706390328152,
  height: 0.5413242009132421}
- {id: 3, label: HEAD_UPARM, length: 0.10104320800719364, volume: 0.18091537132987912,
  height: 0.8972602739726028}
- {id: 4, label: LEG_A, length: 0.23212701972370944, volume: 0.12797927461139896,
  height: 0.17694063926940645}
- {id: 5, label: ARM_A, length: 0.18335463049841733, volume: 0.11113989637305699,
  height: 0.7265981735159818}
- {id: 6, label: LEG_B, length: 0.18611954258006708, volume: 0.13238341968911918,
  height: 0.23972602739726032}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
