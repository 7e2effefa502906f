id: syn-1031
topology: ARM+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LOWARM_A, length: 0.07987055240019332, volume: 0.07534365756046633,
  height: 0.7173423423423424}
- {id: 1, label: LOWARM_B, length: 0.027318991993023546, volume: 0.028884635461980165,
  height: 0.7027027027027027}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.1337320906259627, volume: 0.2544805985731686,
  height: 0.8648648648648649}
- {id: 3, label: BODY, length: 0.027318991993023515, volume: 0.030189664172611798,
  height: 0.6468468468468468}
- {id: 4, label: ARM_A, length: 0.18654848222252607, volume: 0.11753958587088917,
  height: 0.6701701701701701}
- {id: 5, label: BODY_LEGS, length: 0.31234312737921816, volume: 0.31485992691839226,
  height: 0.2920420420420421}
- {id: 6, label: LEG_A, length: 0.043586892579301, volume: 0.0632503915086132, height: 0.5885885885885885}
- {id: 7, label: LEG_B, length: 0.18928087080675166, volume: 0.11545153993387856,
  height: 0.42207207207207226}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
