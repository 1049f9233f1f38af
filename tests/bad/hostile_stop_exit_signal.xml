<!-- expect: 4: stop: exit=139: a stop condition exits with 0 or a code from 10 to 125 (1 to 8 are fdcrun's own, 126 and up a shell reads as a failure to run or a signal) -->
<diagram name="a stop that a shell would take for a segmentation fault">
  <block type="Clock" name="t"/>
  <stop signal="t.y" above="1" exit="139"/>
</diagram>
