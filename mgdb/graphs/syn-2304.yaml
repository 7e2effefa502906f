id: syn-2304
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
nodes:
- {id: 0, label: LOWARM_B, length: 0.09530625631669444, volume: 0.07907706093189965,
  height: 0.6101651186790505}
- {id: 1, label: LOWBODY, length: 0.07477097434251115, volume: 0.04756571087216248,
  height: 0.7129488158899923}
- {id: 2, label: ARM_B, length: 0.07478038425768843, volume: 0.061529271206690564,
  height: 0.785427807486631}
- {id: 3, label: LEG_B, length: 0.1862671726823607, volume: 0.21542712066905614, height: 0.2787493375728669}
- {id: 4, label: LOWBODY, length: 0.05959835061142175, volume: 0.09647550776583035,
  height: 0.6324215000685588}
- {id: 5, label: HEAD, length: 0.07369767595598838, volume: 0.1320191158900836, height: 0.8747771836007131}
- {id: 6, label: UNLABELED, length: 0.015503432059051286, volume: 0.008960573476702509,
  height: 0.5065359477124184}
- {id: 7, label: LEG_A, length: 0.17925611342562556, volume: 0.18137694145758662,
  height: 0.24773755656108595}
- {id: 8, label: BODY, length: 0.07477097434251116, volume: 0.04652031063321385, height: 0.7129488158899924}
- {id: 9, label: ARM_A, length: 0.07478038425768842, volume: 0.0612305854241338, height: 0.785427807486631}
- {id: 10, label: LOWARM_A, length: 0.09126828174845869, volume: 0.06981780167264039,
  height: 0.611111111111111}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 8]
- [1, 9]
- [2, 4]
- [2, 5]
- [2, 8]
- [2, 9]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 8]
- [4, 9]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 10]
- [7, 10]
- [8, 9]
- [8, 10]
- [9, 10]
