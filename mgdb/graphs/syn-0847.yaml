id: syn-0847
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17843241457437387, volume: 0.10445926966292135,
  height: 0.6058823529411763}
- {id: 1, label: BODY, length: 0.07310571024806926, volume: 0.18232092696629212, height: 0.5647058823529412}
- {id: 2, label: UNLABELED, length: 0.012009652346602269, volume: 0.006759129213483146,
  height: 0.6588235294117647}
- {id: 3, label: HEAD, length: 0.09268156998544064, volume: 0.12420997191011235, height: 0.7640138408304499}
- {id: 4, label: ARM_A, length: 0.16493687571389978, volume: 0.11130617977528089,
  height: 0.8298039215686274}
- {id: 5, label: LEG_B, length: 0.24097105194198742, volume: 0.23516502808988762,
  height: 0.22046035805626593}
- {id: 6, label: LEG_A, length: 0.2378627251896266, volume: 0.23577949438202245, height: 0.22046035805626593}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
