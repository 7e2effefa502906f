id: syn-2280
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.10518126500629166, volume: 0.08820220505512638,
  height: 0.6774509803921569}
- {id: 1, label: BODY, length: 0.08865712778659998, volume: 0.1269031725793145, height: 0.6029411764705882}
- {id: 2, label: UNLABELED, length: 0.015324273257452078, volume: 0.002400060001500038,
  height: 0.7058823529411765}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11640615376350631, volume: 0.22515562889072227,
  height: 0.8602941176470587}
- {id: 4, label: LEG_B, length: 0.2768257007760151, volume: 0.24158103952598817, height: 0.2790143084260731}
- {id: 5, label: ARM_A, length: 0.11919092345176568, volume: 0.09480237005925149,
  height: 0.684640522875817}
- {id: 6, label: LEG_A, length: 0.2784145559583693, volume: 0.22095552388809725, height: 0.25441176470588234}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
