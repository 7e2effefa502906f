id: syn-0920
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 2
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.11012434527207751, volume: 0.0935898512979921, height: 0.8364222401289283}
- {id: 1, label: HEAD_UPARM, length: 0.06258009212282355, volume: 0.12038981769301857,
  height: 0.9246575342465753}
- {id: 2, label: LOWBODY, length: 0.0258271770382906, volume: 0.021171133327732506,
  height: 0.821917808219178}
- {id: 3, label: LOWBODY, length: 0.07737257192813372, volume: 0.15953961186255566,
  height: 0.6637312459230267}
- {id: 4, label: LEG_B, length: 0.24647711914760487, volume: 0.2296899941191296, height: 0.2627028077334109}
- {id: 5, label: LOWBODY, length: 0.020381494315754697, volume: 0.014618163488196253,
  height: 0.773972602739726}
- {id: 6, label: BODY, length: 0.07973152522811668, volume: 0.031672687557758546,
  height: 0.9029680365296806}
- {id: 7, label: ARM_A, length: 0.11207676234698707, volume: 0.09804251029152315,
  height: 0.8485940879596249}
- {id: 8, label: LEG_A, length: 0.22712816690120813, volume: 0.22095270099974795,
  height: 0.3533969835339698}
- {id: 9, label: UNLABELED, length: 0.023234892426666834, volume: 0.009493405023943543,
  height: 0.9006849315068495}
- {id: 10, label: UNLABELED, length: 0.015065853272336168, volume: 0.0008401243384020835,
  height: 0.904109589041096}
edges:
- [0, 3]
- [0, 5]
- [0, 6]
- [0, 10]
- [1, 2]
- [1, 6]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 8]
- [4, 8]
- [5, 7]
- [6, 10]
- [7, 9]
- [7, 10]
- [9, 10]
