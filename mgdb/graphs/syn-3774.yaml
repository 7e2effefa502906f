id: syn-3774
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 750
nodes:
- {id: 0, label: ARM_B, length: 0.14626919933828278, volume: 0.10212654239957993,
  height: 0.7549175970228601}
- {id: 1, label: LEG_B, length: 0.24012062326224595, volume: 0.24809661328432658,
  height: 0.2913204062788551}
- {id: 2, label: HEAD, length: 0.08418841499971441, volume: 0.12431084274087685, height: 0.9015594541910331}
- {id: 3, label: BODY, length: 0.07275058728122115, volume: 0.1608033604620635, height: 0.6906432748538012}
- {id: 4, label: LEG_A, length: 0.25359376165303105, volume: 0.25518508794959305,
  height: 0.28340080971659914}
- {id: 5, label: ARM_A, length: 0.1726022251896975, volume: 0.10868994486741926, height: 0.7688888888888888}
- {id: 6, label: UNLABELED, length: 0.03047518827580723, volume: 0.0007876082961407192,
  height: 0.8385964912280703}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [5, 6]
