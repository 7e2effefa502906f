id: syn-4678
topology: ARM+BODY+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 645
nodes:
- {id: 0, label: ARM_A, length: 0.17017793291785765, volume: 0.10033805653456089,
  height: 0.7441558441558442}
- {id: 1, label: BODY, length: 0.03456031598484273, volume: 0.04049485722505934, height: 0.7207792207792209}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.11691050683795598, volume: 0.21319139754009925,
  height: 0.8766233766233765}
- {id: 3, label: BODY_LEGS, length: 0.07805778308558056, volume: 0.18370135941883045,
  height: 0.5968253968253968}
- {id: 4, label: LEG_B, length: 0.24501733862378483, volume: 0.1881608285981443, height: 0.22450417799255004}
- {id: 5, label: LOWARM_A, length: 0.13058750428875615, volume: 0.09206646047615623,
  height: 0.6157024793388429}
- {id: 6, label: LEG_A, length: 0.2246886182612221, volume: 0.1820470402071495, height: 0.241017316017316}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
