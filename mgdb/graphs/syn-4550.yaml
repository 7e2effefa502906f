id: syn-4550
topology: ARM+BODY+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 15
nodes:
- {id: 0, label: ARM_A, length: 0.13425406264840944, volume: 0.09034267912772587,
  height: 0.7099937733499375}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.11236525973440109, volume: 0.18951194184839046,
  height: 0.8693493150684931}
- {id: 2, label: LEG_B, length: 0.21074421681111766, volume: 0.19479058497750087,
  height: 0.2402667627974045}
- {id: 3, label: BODY, length: 0.07094719045733992, volume: 0.1409657320872274, height: 0.6314541622760801}
- {id: 4, label: LEG_A, length: 0.02258020360467591, volume: 0.036690896503980615,
  height: 0.5222602739726028}
- {id: 5, label: BODY_ARM, length: 0.1130181563373048, volume: 0.12400484596746279,
  height: 0.6891619661563254}
- {id: 6, label: LEG_B, length: 0.21373899924679182, volume: 0.13672551055728627,
  height: 0.22084413180303591}
- {id: 7, label: LEG_A, length: 0.12235191115995936, volume: 0.08696780893042576,
  height: 0.4982876712328766}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 7]
- [6, 7]
