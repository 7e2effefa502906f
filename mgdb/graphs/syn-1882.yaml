id: syn-1882
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.2079590318398709, volume: 0.1949054761693441, height: 0.22995126273814806}
- {id: 1, label: ARM_B, length: 0.1990738745259386, volume: 0.15789473684210525, height: 0.6562344759066071}
- {id: 2, label: LOWBODY, length: 0.01876938148986223, volume: 0.019969823378006568,
  height: 0.4590163934426229}
- {id: 3, label: BODY, length: 0.06773222087084176, volume: 0.15496582941333095, height: 0.5912568306010929}
- {id: 4, label: HEAD, length: 0.08338045033590714, volume: 0.11138723706399219, height: 0.8678881388621025}
- {id: 5, label: LOWARM_A, length: 0.02243404819492569, volume: 0.029644093370018634,
  height: 0.4557377049180327}
- {id: 6, label: ARM_A, length: 0.1991247520162519, volume: 0.14671163575042157, height: 0.6542473919523099}
- {id: 7, label: LEG_A, length: 0.20152624072640185, volume: 0.18452116801278068,
  height: 0.2243313201035376}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
