id: syn-4132
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_A, length: 0.1605794992215744, volume: 0.08924365349384977, height: 0.8713942307692306}
- {id: 1, label: HEAD, length: 0.061489501972250483, volume: 0.10154409840355927,
  height: 0.965625}
- {id: 2, label: BODY, length: 0.0214271993038673, volume: 0.029704265898979326, height: 0.8828124999999999}
- {id: 3, label: LOWBODY, length: 0.0935207383833435, volume: 0.24155980109918868,
  height: 0.75}
- {id: 4, label: ARM_B, length: 0.18671439004648152, volume: 0.10115153101282387,
  height: 0.7168560606060607}
- {id: 5, label: LEG_A, length: 0.20663437792204722, volume: 0.20858414027741431,
  height: 0.4646139705882353}
- {id: 6, label: LEG_B, length: 0.2299953076481615, volume: 0.22690395184506673, height: 0.3068181818181819}
- {id: 7, label: UNLABELED, length: 0.03963898550227402, volume: 0.001308557969118032,
  height: 0.4799107142857143}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 7]
- [5, 6]
