id: syn-3000
topology: ARM*2+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 1
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20232109034384743, volume: 0.10286312327128654,
  height: 0.7184668989547038}
- {id: 1, label: BODY_ARM, length: 0.09473197231007117, volume: 0.19152276295133436,
  height: 0.6768292682926829}
- {id: 2, label: UNLABELED, length: 0.01395138821553433, volume: 0.006129924497271436,
  height: 0.7926829268292683}
- {id: 3, label: HEAD, length: 0.0902977015129888, volume: 0.12528967631008445, height: 0.9024390243902439}
- {id: 4, label: LEG_B, length: 0.2682016520580007, volume: 0.24601928683561333, height: 0.28098556495769045}
- {id: 5, label: ARM_A, length: 0.05072270624076759, volume: 0.08768782238169992,
  height: 0.7818428184281844}
- {id: 6, label: LEG_A, length: 0.2797734893187901, volume: 0.24048740375270986, height: 0.32372505543237245}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
