id: syn-1119
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l+arm_raised_l+rest
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
  left_arm_pose: arm_raised_l
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.028635506993069285, volume: 0.000696560731388768,
  height: 0.5023809523809525}
- {id: 1, label: ARM_B, length: 0.1719704905210986, volume: 0.1086634740966478, height: 0.6262210012210012}
- {id: 2, label: LEG_B, length: 0.23371900013841918, volume: 0.22237701349586414,
  height: 0.23214285714285715}
- {id: 3, label: LOWBODY, length: 0.07978543710061302, volume: 0.2063561166739225,
  height: 0.5540674603174603}
- {id: 4, label: BODY, length: 0.018756619936479566, volume: 0.022899434044405746,
  height: 0.6679894179894179}
- {id: 5, label: HEAD, length: 0.07419376723763993, volume: 0.12276882890727035, height: 0.7675736961451247}
- {id: 6, label: LEG_A, length: 0.23817333241275115, volume: 0.23099695254680017,
  height: 0.2213718820861678}
- {id: 7, label: ARM_A, length: 0.15476584565992935, volume: 0.08524161950370049,
  height: 0.8450911228689009}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
