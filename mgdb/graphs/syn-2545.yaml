id: syn-2545
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16488590501336908, volume: 0.09867784585617542,
  height: 0.7842724978973927}
- {id: 1, label: LEG_B, length: 0.27416704888168575, volume: 0.2580887885628292, height: 0.2706703482129161}
- {id: 2, label: BODY, length: 0.08486547185450842, volume: 0.19262603461249056, height: 0.6953610712577715}
- {id: 3, label: HEAD, length: 0.0791030874956181, volume: 0.10878211329678597, height: 0.9077743902439025}
- {id: 4, label: LEG_A, length: 0.23517062301798755, volume: 0.24497473933139843,
  height: 0.4590901228161216}
- {id: 5, label: ARM_A, length: 0.1618078637368311, volume: 0.09685047834032032, height: 0.7838519764507991}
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
