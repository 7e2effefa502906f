id: syn-1670
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.037577692770628, volume: 0.004765056254136334,
  height: 0.7432432432432432}
- {id: 1, label: ARM_B, length: 0.16779315376233095, volume: 0.09503639973527464,
  height: 0.816722972972973}
- {id: 2, label: BODY, length: 0.08466963245417577, volume: 0.19483785572468562, height: 0.6828078078078079}
- {id: 3, label: HEAD, length: 0.06621166220879401, volume: 0.10986101919258769, height: 0.9111969111969112}
- {id: 4, label: LEG_B, length: 0.23833628791631045, volume: 0.2471211118464593, height: 0.2670326576576577}
- {id: 5, label: ARM_A, length: 0.18779320531391, volume: 0.1528788881535407, height: 0.7327106518282988}
- {id: 6, label: LEG_A, length: 0.21761836557385084, volume: 0.19549966909331568,
  height: 0.27639849151477053}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
