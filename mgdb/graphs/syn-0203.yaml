id: syn-0203
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_C, length: 0.29828206503422133, volume: 0.18590413618037926,
  height: 0.7964383561643836}
- {id: 1, label: LEG_B, length: 0.23566919771972358, volume: 0.24324324324324323,
  height: 0.26900933095096274}
- {id: 2, label: LOWBODY, length: 0.07159938564232597, volume: 0.04808123040167239,
  height: 0.6775553213909377}
- {id: 3, label: BODY, length: 0.03135217624090999, volume: 0.019411676870240403,
  height: 0.857795172863666}
- {id: 4, label: LOWBODY, length: 0.04029069407950238, volume: 0.0886964312378677,
  height: 0.6358447488584474}
- {id: 5, label: HEAD, length: 0.04557130472267345, volume: 0.08630730177691502, height: 0.9374429223744292}
- {id: 6, label: LOWBODY, length: 0.036809172846312875, volume: 0.07869195162012842,
  height: 0.7345890410958903}
- {id: 7, label: LOWBODY, length: 0.026878458847579445, volume: 0.020456921009407197,
  height: 0.8337899543378996}
- {id: 8, label: LEG_A, length: 0.21354754486675107, volume: 0.22920710766014632,
  height: 0.44661883018047405}
edges:
- [0, 6]
- [0, 7]
- [1, 4]
- [1, 8]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [5, 7]
- [6, 7]
