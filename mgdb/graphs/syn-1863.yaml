id: syn-1863
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1312146930613667, volume: 0.09326107857704749, height: 0.6333045729076792}
- {id: 1, label: LEG_B, length: 0.27969060684040087, volume: 0.27016869154794165,
  height: 0.2530987604958017}
- {id: 2, label: BODY, length: 0.06690256743200605, volume: 0.08216065029280659, height: 0.5833333333333333}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.1158674052554248, volume: 0.20120618827025613,
  height: 0.8515962036238136}
- {id: 4, label: LEG_A, length: 0.2751100343494349, volume: 0.2569705445328206, height: 0.2474629195940672}
- {id: 5, label: ARM_A, length: 0.1312146930613667, volume: 0.09623284677912772, height: 0.6333045729076792}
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
