id: syn-0477
topology: ARM*2+BODY+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2668529979163671, volume: 0.2580931263858093, height: 0.2727272727272727}
- {id: 1, label: BODY_ARM, length: 0.07606035114242667, volume: 0.15798226164079823,
  height: 0.6597222222222222}
- {id: 2, label: LEG_A, length: 0.2926939091689062, volume: 0.2467849223946785, height: 0.26604938271604933}
- {id: 3, label: ARM_B, length: 0.16392797231558384, volume: 0.09456762749445675,
  height: 0.6995884773662551}
- {id: 4, label: BODY, length: 0.025911985946842533, volume: 0.018292682926829267,
  height: 0.7777777777777777}
- {id: 5, label: HEAD, length: 0.08823928352280412, volume: 0.13891352549889135, height: 0.9027777777777778}
- {id: 6, label: ARM_A, length: 0.08631349998706961, volume: 0.08536585365853659,
  height: 0.7245370370370371}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
