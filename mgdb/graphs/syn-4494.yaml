id: syn-4494
topology: ARM+BODY_LEGS+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1635
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1635
nodes:
- {id: 0, label: UNLABELED, length: 0.04040570045061923, volume: 0.0019310102694637056,
  height: 0.5585585585585585}
- {id: 1, label: ARM_A, length: 0.12812639387568517, volume: 0.08689546212586677,
  height: 0.6740858505564388}
- {id: 2, label: LEG_B, length: 0.2493473170827103, volume: 0.1606249451417537, height: 0.21804236669101532}
- {id: 3, label: HEAD_UPARM, length: 0.10816918802753589, volume: 0.20556482050381814,
  height: 0.8851351351351352}
- {id: 4, label: BODY_LEGS, length: 0.06898346627739164, volume: 0.14745896603177389,
  height: 0.5341591591591591}
- {id: 5, label: LEG_A, length: 0.23157961742171299, volume: 0.16589133678574564,
  height: 0.22484984984984982}
- {id: 6, label: BODY_UPARM, length: 0.07952518078361707, volume: 0.142368120775915,
  height: 0.6951951951951951}
- {id: 7, label: LOWARM_A, length: 0.09386313608072766, volume: 0.08926533836566312,
  height: 0.5765765765765766}
edges:
- [0, 1]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
