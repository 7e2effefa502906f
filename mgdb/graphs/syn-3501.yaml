id: syn-3501
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.21398582722811818, volume: 0.18897164824603555,
  height: 0.39053776079929475}
- {id: 1, label: ARM_B, length: 0.19428102766018965, volume: 0.17437530033637674,
  height: 0.7284694332887104}
- {id: 2, label: LOWBODY, length: 0.010972134475422515, volume: 0.014296011532916866,
  height: 0.5582329317269077}
- {id: 3, label: LOWBODY, length: 0.07120928999705618, volume: 0.1273426237385872,
  height: 0.6631230805575242}
- {id: 4, label: BODY, length: 0.015594498272147149, volume: 0.016938971648246034,
  height: 0.783132530120482}
- {id: 5, label: UNLABELED, length: 0.010972134475422522, volume: 0.005706391158097069,
  height: 0.5542168674698795}
- {id: 6, label: HEAD, length: 0.07857979882681208, volume: 0.11623017779913503, height: 0.9031419796834397}
- {id: 7, label: LEG_A, length: 0.2232717963406327, volume: 0.20248678519942337, height: 0.2544873371035161}
- {id: 8, label: ARM_A, length: 0.18113349272419893, volume: 0.15365209034118213,
  height: 0.7240727616347744}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 8]
