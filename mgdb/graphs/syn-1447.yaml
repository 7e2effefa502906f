id: syn-1447
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19058169964386004, volume: 0.09326630506680778,
  height: 0.8181818181818181}
- {id: 1, label: LEG_B, length: 0.23037162655986398, volume: 0.2645852626008731, height: 0.23484559664506288}
- {id: 2, label: BODY, length: 0.07559015717509385, volume: 0.1877232438153195, height: 0.5748633879781421}
- {id: 3, label: HEAD, length: 0.09324474426342053, volume: 0.1143008334435772, height: 0.859744990892532}
- {id: 4, label: LEG_A, length: 0.23362873822969982, volume: 0.2509591215769281, height: 0.23484559664506288}
- {id: 5, label: ARM_A, length: 0.17658303412806176, volume: 0.08916523349649425,
  height: 0.81544156530936}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
