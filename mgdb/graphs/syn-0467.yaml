id: syn-0467
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18551732300541732, volume: 0.10092819801557666,
  height: 0.6734006734006736}
- {id: 1, label: UNLABELED, length: 0.013119648996778801, volume: 0.004907713645577723,
  height: 0.8101851851851851}
- {id: 2, label: HEAD, length: 0.07817261054568028, volume: 0.12439987197268751, height: 0.9097222222222223}
- {id: 3, label: BODY, length: 0.1032312706103237, volume: 0.2700309399338526, height: 0.6800682261208577}
- {id: 4, label: ARM_A, length: 0.1333841447128003, volume: 0.09826096233863224, height: 0.8082010582010584}
- {id: 5, label: LEG_B, length: 0.2593663616263042, volume: 0.2082577616558199, height: 0.24726430976430971}
- {id: 6, label: LEG_A, length: 0.2272086405026954, volume: 0.19321455243785343, height: 0.25837742504409167}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
