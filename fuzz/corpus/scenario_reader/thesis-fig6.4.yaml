# Thesis Fig. 6.4 (chapter 6, SP2E: iRobot Creates under Vicon, vP/vE = 1.5, r = 0.5 m; the
# thesis' experiment captured the closest evader 0.443 m from the safe house). The thesis prints
# no initial positions; as its figures place them: the pursuer near the safe house, the
# evaders on the left edge (docs/closed-loop.md "The thesis' robot cases").
arena: {width: 5.0, height: 5.0}
safe_house: {center: [5.0, 2.5], radius: 1.25}
pursuer: {position: [4.0, 2.5], speed: 0.15, capture_radius: 0.5}
evaders:
  speed: 0.1
  positions: [[0.0, 1.5], [0.0, 4.0]]
