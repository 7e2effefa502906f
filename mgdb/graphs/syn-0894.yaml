id: syn-0894
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2571126610215134, volume: 0.26003972709214956, height: 0.236617183985605}
- {id: 1, label: LOWBODY, length: 0.07816678608675319, volume: 0.18697642283444163,
  height: 0.5783625730994151}
- {id: 2, label: ARM_B, length: 0.1517862831191179, volume: 0.08886777787373694, height: 0.8666666666666667}
- {id: 3, label: LEG_A, length: 0.22058647384503444, volume: 0.23041713446757056,
  height: 0.2477507872244714}
- {id: 4, label: BODY, length: 0.015936366104020886, volume: 0.01891355039295276,
  height: 0.6871345029239766}
- {id: 5, label: ARM_A, length: 0.15619167209155976, volume: 0.09163140167544692,
  height: 0.7610461338531516}
- {id: 6, label: HEAD, length: 0.07150907174608977, volume: 0.1198721823991709, height: 0.7891363022941971}
- {id: 7, label: UNLABELED, length: 0.020279415399751706, volume: 0.0008636324380343726,
  height: 0.913377192982456}
- {id: 8, label: UNLABELED, length: 0.028431270586159005, volume: 0.002418170826496243,
  height: 0.9201754385964911}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
