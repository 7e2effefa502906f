id: syn-3483
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.11133185607616193, volume: 0.09252051021019221,
  height: 0.6718518518518519}
- {id: 1, label: LEG_B, length: 0.28775701091684536, volume: 0.23576262051619853,
  height: 0.2565925925925926}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.14382312599405778, volume: 0.2645667405233846,
  height: 0.8266666666666667}
- {id: 3, label: UNLABELED, length: 0.014610828371564848, volume: 0.0046110545541649195,
  height: 0.64}
- {id: 4, label: BODY, length: 0.04972067054865318, volume: 0.08108269956284805, height: 0.5733333333333333}
- {id: 5, label: LEG_A, length: 0.27293368248303385, volume: 0.23127133361279115,
  height: 0.2714893617021278}
- {id: 6, label: ARM_A, length: 0.11982282560968308, volume: 0.09018504102042037,
  height: 0.6687719298245614}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
