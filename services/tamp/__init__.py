"""tamp: Pick / DropAbove / Release / GoHome / LookAway / LookBack: grasp synthesis, pinocchio IK, OMPL plans.

Modules, one idea each:

* ``core`` — :class:`~services.tamp.core.TampCore`, the RPC core: actions executed through a
  robot-bridge client, typed :class:`~pigey_protocol.messages.common.FailureCode` results;
* ``model`` — the planning model built from perceived detections only (boxes, points, open
  containers as walls and a floor);
* ``grasps`` — top-down / angled antipodal and rim grasp candidates, ranked;
* ``plans`` — pick and place as checked segments (transit, approach, lift, descent, retreat);
* ``planner`` — OMPL RRTConnect with simplification; ``timing`` — time parameterisation;
* ``collision`` — the MuJoCo collision model of the robot, table, obstacles and held object;
* ``local`` — an in-process client over a core; ``service`` — the runtime factory.

Kinematics (FK, Jacobian, IK of the FR3 + 2F-85 TCP) live in :mod:`pigey.kinematics`.
"""
