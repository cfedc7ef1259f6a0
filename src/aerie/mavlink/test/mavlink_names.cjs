// Field names: ours are common.xml's (snake_case); mavlink-mappings writes them camelCase, and
// its newer versions name COMMAND_LONG / COMMAND_INT's parameters _param1.._param7 (x, y, z of
// COMMAND_INT being _param5.._param7).
'use strict';
const camel = (snake) => snake.replace(/_([a-z0-9])/g, (_, c) => c.toUpperCase());
const COMMAND_ALIASES = { x: '_param5', y: '_param6', z: '_param7' };

function sameName(messageName, ours, theirs) {
  if (camel(ours) === theirs) return true;
  if (messageName !== 'COMMAND_LONG' && messageName !== 'COMMAND_INT') return false;
  return theirs === `_${ours}` || COMMAND_ALIASES[ours] === theirs;
}

module.exports = { camel, sameName };
