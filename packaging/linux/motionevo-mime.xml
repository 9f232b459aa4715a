<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-motionevo">
    <comment>MotionEvo project</comment>
    <sub-class-of type="application/json"/>
    <icon name="motionevo"/>
    <glob pattern="*.motionevo"/>
  </mime-type>
</mime-info>
